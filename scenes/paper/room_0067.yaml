format: pipetool/scene-1
name: room_0067
cell: 0.1
room: [6.4, 7.3, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.6]
- kind: column
  min: [0.0, 6.6, 0.0]
  max: [0.7, 7.3, 3.6]
- kind: column
  min: [0.0, 3.2, 0.0]
  max: [0.7, 3.9, 3.6]
- kind: column
  min: [5.7, 0.0, 0.0]
  max: [6.4, 0.7, 3.6]
- kind: column
  min: [5.7, 6.6, 0.0]
  max: [6.4, 7.3, 3.6]
- kind: column
  min: [5.7, 3.2, 0.0]
  max: [6.4, 3.9, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [6.4, 0.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 7.0, 2.8]
  max: [6.4, 7.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.8]
  max: [0.3, 7.3, 3.6]
  role: main
- kind: beam
  min: [6.1, 0.0, 2.8]
  max: [6.4, 7.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.8]
  max: [6.4, 3.7, 3.6]
  role: main
- kind: beam
  min: [0.0, 3.2, 3.3]
  max: [6.4, 3.4, 3.6]
  role: secondary
- kind: beam
  min: [0.0, 5.4, 3.3]
  max: [6.4, 5.6, 3.6]
  role: secondary
pipes:
- id: p1
  start: [4.25, 0.0, 1.55]
  end: [2.55, 7.3, 1.15]
  diameter: 0.1
