format: pipetool/scene-1
name: room_0094
cell: 0.1
room: [9.7, 9.4, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.6]
- kind: column
  min: [0.0, 8.9, 0.0]
  max: [0.5, 9.4, 3.6]
- kind: column
  min: [0.0, 4.5, 0.0]
  max: [0.5, 5.0, 3.6]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.7, 0.5, 3.6]
- kind: column
  min: [9.2, 8.9, 0.0]
  max: [9.7, 9.4, 3.6]
- kind: column
  min: [9.2, 4.5, 0.0]
  max: [9.7, 5.0, 3.6]
- kind: column
  min: [4.3, 0.0, 0.0]
  max: [4.8, 0.5, 3.6]
- kind: column
  min: [4.3, 8.9, 0.0]
  max: [4.8, 9.4, 3.6]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [9.7, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 9.0, 3.0]
  max: [9.7, 9.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.4, 9.4, 3.6]
  role: main
- kind: beam
  min: [9.3, 0.0, 3.0]
  max: [9.7, 9.4, 3.6]
  role: main
- kind: beam
  min: [4.3, 0.0, 3.0]
  max: [4.7, 9.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 4.5, 3.0]
  max: [9.7, 4.9, 3.6]
  role: main
- kind: beam
  min: [0.0, 3.4, 3.3]
  max: [9.7, 3.7, 3.6]
  role: secondary
- kind: beam
  min: [0.0, 6.5, 3.3]
  max: [9.7, 6.8, 3.6]
  role: secondary
pipes:
- id: p1
  start: [1.05, 9.4, 2.25]
  end: [0.0, 5.25, 2.75]
  diameter: 0.1
