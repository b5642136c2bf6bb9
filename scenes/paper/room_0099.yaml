format: pipetool/scene-1
name: room_0099
cell: 0.1
room: [9.7, 7.4, 3.3]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.3]
- kind: column
  min: [0.0, 6.9, 0.0]
  max: [0.5, 7.4, 3.3]
- kind: column
  min: [0.0, 3.4, 0.0]
  max: [0.5, 3.9, 3.3]
- kind: column
  min: [9.2, 0.0, 0.0]
  max: [9.7, 0.5, 3.3]
- kind: column
  min: [9.2, 6.9, 0.0]
  max: [9.7, 7.4, 3.3]
- kind: column
  min: [9.2, 3.4, 0.0]
  max: [9.7, 3.9, 3.3]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.1, 0.5, 3.3]
- kind: column
  min: [4.6, 6.9, 0.0]
  max: [5.1, 7.4, 3.3]
- kind: column
  min: [4.6, 3.4, 0.0]
  max: [5.1, 3.9, 3.3]
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [9.7, 0.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 7.0, 2.5]
  max: [9.7, 7.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.5]
  max: [0.4, 7.4, 3.3]
  role: main
- kind: beam
  min: [9.3, 0.0, 2.5]
  max: [9.7, 7.4, 3.3]
  role: main
- kind: beam
  min: [4.6, 0.0, 2.5]
  max: [5.0, 7.4, 3.3]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.5]
  max: [9.7, 3.8, 3.3]
  role: main
- kind: beam
  min: [0.0, 2.7, 3.0]
  max: [9.7, 3.0, 3.3]
  role: secondary
- kind: beam
  min: [0.0, 5.1, 3.0]
  max: [9.7, 5.4, 3.3]
  role: secondary
pipes:
- id: p1
  start: [5.75, 0.0, 1.65]
  end: [9.7, 2.15, 2.25]
  diameter: 0.1
