format: pipetool/scene-1
name: room_0043
cell: 0.1
room: [9.6, 9.8, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 4.0]
- kind: column
  min: [0.0, 9.4, 0.0]
  max: [0.4, 9.8, 4.0]
- kind: column
  min: [0.0, 4.2, 0.0]
  max: [0.4, 4.6, 4.0]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.6, 0.4, 4.0]
- kind: column
  min: [9.2, 9.4, 0.0]
  max: [9.6, 9.8, 4.0]
- kind: column
  min: [9.2, 4.2, 0.0]
  max: [9.6, 4.6, 4.0]
- kind: column
  min: [5.0, 0.0, 0.0]
  max: [5.4, 0.4, 4.0]
- kind: column
  min: [5.0, 9.4, 0.0]
  max: [5.4, 9.8, 4.0]
- kind: column
  min: [5.0, 4.2, 0.0]
  max: [5.4, 4.6, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.4]
  max: [9.6, 0.4, 4.0]
  role: main
- kind: beam
  min: [0.0, 9.4, 3.4]
  max: [9.6, 9.8, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.4]
  max: [0.4, 9.8, 4.0]
  role: main
- kind: beam
  min: [9.2, 0.0, 3.4]
  max: [9.6, 9.8, 4.0]
  role: main
- kind: beam
  min: [5.0, 0.0, 3.4]
  max: [5.4, 9.8, 4.0]
  role: main
- kind: beam
  min: [0.0, 4.2, 3.4]
  max: [9.6, 4.6, 4.0]
  role: main
- kind: beam
  min: [3.3, 0.0, 3.6]
  max: [3.6, 9.8, 4.0]
  role: secondary
- kind: beam
  min: [6.4, 0.0, 3.6]
  max: [6.7, 9.8, 4.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 6.25, 1.25]
  end: [2.45, 9.8, 2.75]
  diameter: 0.1
